//! The model behind the desktop and browser app, with no window and no pixels: it owns the
//! running simulation and turns the panel's requests into changes of it.
//!
//! The simulation is a [`Session`], the same handle the trainer plays on: the app's view and
//! panel read it and send it [`UiAction`]s, which become the session's commands, so what a
//! person watches is exactly what `train` computes for the same seed and config. A change of team size, team kind, seed or any
//! other structural field rebuilds it (keeping each team's policy when it still fits); the
//! weights, the rule ε's thresholds and the learning rates are copied into the running
//! match by [`Front::sync_live`] and take effect on its next decision cycle.
//!
//! Everything here runs in tests on a plain [`Front`], which is how the panel's state
//! changes are tested without a window.

use std::collections::VecDeque;
use std::time::Duration;

use bevy::math::Vec2;
use bevy::platform::time::Instant;

use crate::files::{EVAL_FILE, parse_policy, text_of, write_atomic};
use crate::logic::attempts::KickClass;
use crate::logic::config::{ConfigError, SimConfig, TeamKind};
use crate::logic::pitch::{Pitch, RobotId, Team};
use crate::logic::policy::TeamPolicy;
use crate::logic::team::PerTeam;
use crate::rerun::{Rerun, read_policy};
use crate::sim::metrics::EvalRow;
use crate::sim::{BetaSchedule, GameReport, GameStats, Learning, Session, StepView};
pub use crate::sim::{Clock, Inspection, RobotView};

mod player;
pub use player::{MARK_FRAMES as REPLAY_MARK_FRAMES, Player, REPLAY_SPEEDS, ReplayKick};

/// Where the desktop app saves a recorded game by default.
pub const DEFAULT_REPLAY_PATH: &str = "aspl-soccer.replay.gz";

/// The trained policies the app starts with, gzipped policy files: `scripts/train-assets.sh`
/// makes them with `aspl-soccer train` (ASPL blue against pure-Q yellow, 5 v 5) and they are
/// compiled into the native binary, so the desktop app needs no files to show trained play.
/// The browser build fetches the same files from beside the page instead
/// ([`SITE_POLICIES`]): they are most of a megabyte the module need not carry.
#[cfg(not(target_arch = "wasm32"))]
pub static EMBEDDED_POLICIES: [&[u8]; 2] = [
    include_bytes!("../assets/policies/blue.policy.json.gz"),
    include_bytes!("../assets/policies/yellow.policy.json.gz"),
];

/// Where the site serves the trained policies, relative to the page (`web/build.sh` copies
/// `assets/policies` there): blue's, then yellow's.
pub const SITE_POLICIES: [&str; 2] = [
    "policies/blue.policy.json.gz",
    "policies/yellow.policy.json.gz",
];

/// The frozen checkpoint evaluation of the embedded policies' training run (its
/// `eval.csv`), which the panel plots.
pub static EMBEDDED_EVAL_CSV: &str = include_str!("../assets/policies/eval.csv");

/// Reads an `eval.csv` (the rows `train` writes).
pub fn parse_eval_csv(text: &str) -> Result<Vec<EvalRow>, String> {
    csv::Reader::from_reader(text.as_bytes())
        .deserialize()
        .collect::<Result<_, _>>()
        .map_err(|e| format!("not a valid eval.csv: {e}"))
}

/// How fast the simulation runs against the wall clock.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Speed {
    /// Real time: 60 physics steps (10 decision cycles) per second.
    X1,
    /// Four times real time.
    X4,
    /// Sixteen times real time.
    X16,
    /// As many steps as fit in the frame's budget.
    Max,
}

impl Speed {
    /// Every speed, in the panel's order.
    pub const ALL: [Speed; 4] = [Speed::X1, Speed::X4, Speed::X16, Speed::Max];

    /// Its label.
    pub fn label(self) -> &'static str {
        match self {
            Speed::X1 => "1x",
            Speed::X4 => "4x",
            Speed::X16 => "16x",
            Speed::Max => "max",
        }
    }

    /// Times real time, or `None` for as fast as possible.
    pub fn factor(self) -> Option<f64> {
        match self {
            Speed::X1 => Some(1.0),
            Speed::X4 => Some(4.0),
            Speed::X16 => Some(16.0),
            Speed::Max => None,
        }
    }
}

impl std::str::FromStr for Speed {
    type Err = String;

    /// A speed by its label (`1x`, `4x`, `16x`, `max`): the command line's and the URL's.
    fn from_str(s: &str) -> Result<Speed, String> {
        Speed::ALL
            .into_iter()
            .find(|v| v.label() == s)
            .ok_or_else(|| format!("`{s}` is not a speed: use 1x, 4x, 16x or max"))
    }
}

/// A request from the panel, the keyboard or the mouse.
#[derive(Clone, Debug, PartialEq)]
pub enum UiAction {
    /// Abandon the current game and kick off a new one (same match, same policies).
    NewGame,
    /// Rebuild the match from the draft config (team sizes, kinds, seed, every field).
    Rebuild,
    /// Robots per team (both teams); rebuilds the match.
    SetTeamSize(usize),
    /// A team's kind; rebuilds the match.
    SetKind(Team, TeamKind),
    /// The seed of every random draw; rebuilds the match.
    SetSeed(u64),
    /// Learning on or off for a team, from now on.
    SetLearning(Team, bool),
    /// Pause or run.
    SetPaused(bool),
    /// Run one decision cycle (while paused).
    StepCycle,
    /// The speed.
    SetSpeed(Speed),
    /// Put the four potential coefficients back to the paper's values.
    ResetWeights,
    /// Put the rule ε (thresholds and rules) back to its defaults.
    ResetRule,
    /// Put the learning hyper-parameters back to their defaults.
    ResetLearning,
    /// Read a RON config file into the draft and rebuild.
    LoadConfig(std::path::PathBuf),
    /// A config file's contents (from the browser's file picker), named for the messages;
    /// rebuilds.
    LoadConfigBytes(String, Vec<u8>),
    /// Write the running config as RON.
    SaveConfig(std::path::PathBuf),
    /// Load a team's policy from a file.
    LoadPolicy(Team, std::path::PathBuf),
    /// A policy file's contents (from the browser's file picker), named for the messages.
    LoadPolicyBytes(Team, String, Vec<u8>),
    /// Save a team's policy (the same format `train` writes).
    SavePolicy(Team, std::path::PathBuf),
    /// Fresh, untrained tables for a team.
    ForgetPolicy(Team),
    /// Inspect a robot (the one driven by the keys when its team is human).
    Select(Option<RobotId>),
    /// Select the next robot of the selected robot's team (Tab).
    SelectNext,
    /// Move the ball here and stop it.
    PlaceBall(Vec2),
    /// Drive the selected robot of a human team: a direction (length ≤ 1) and a kick.
    Drive {
        /// Direction and throttle, in pitch coordinates.
        drive: Vec2,
        /// Kick if the ball is in front.
        kick: bool,
    },
    /// Open a replay file and watch it instead of the live match (which waits, paused).
    OpenReplay(std::path::PathBuf),
    /// A replay file's contents (from the browser's file picker or a URL), named for the
    /// messages.
    OpenReplayBytes(String, Vec<u8>),
    /// Back to the live match.
    CloseReplay,
    /// Put the replay's cursor on this frame (the scrubber).
    SeekReplay(usize),
    /// One frame back (live play: nothing).
    StepBack,
    /// Jump to the replay's next goal.
    NextGoal,
    /// Jump to the replay's next goal or shot.
    NextShot,
    /// Jump back to the replay's previous goal.
    PreviousGoal,
    /// The replay's speed, × real time.
    SetReplaySpeed(f64),
    /// Start recording the game on screen (until the game ends or it is stopped).
    StartRecording,
    /// Stop recording; save the replay to this path, or (`None`) keep it in
    /// [`Front::recorded`] for the browser to download.
    StopRecording(Option<std::path::PathBuf>),
}

/// A line in the panel: what the last file action did, or why it failed.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    /// The text.
    pub text: String,
    /// Whether it reports a failure.
    pub error: bool,
}

/// A kick, shown as a short-lived arrow.
#[derive(Clone, Copy, Debug)]
pub struct KickMark {
    /// Where the ball was kicked from.
    pub at: Vec2,
    /// The ball's new velocity.
    pub velocity: Vec2,
    /// The kicker's team.
    pub team: Team,
    /// Whether it was a pass.
    pub pass: bool,
    /// The frame it happened in.
    pub frame: u64,
    /// The physics step (since the match was built) it happened at.
    pub step: u64,
}

/// A collision, flashed where it happened.
#[derive(Clone, Copy, Debug)]
pub struct CollisionMark {
    /// Where.
    pub at: Vec2,
    /// The frame it happened in.
    pub frame: u64,
    /// The physics step (since the match was built) it happened at.
    pub step: u64,
}

/// Physics steps owed are capped at this much simulated time per frame at a fixed speed, so
/// a slow frame does not snowball into ever longer ones.
const MAX_OWED_S: f64 = 0.25;
/// Kick and collision marks kept for the view.
const MAX_MARKS: usize = 64;
/// Kick marks last this many frames and at most this many physics steps (so that at high
/// speeds they do not pile up); collision marks two thirds of that.
pub const MARK_FRAMES: u64 = 45;
/// See [`MARK_FRAMES`].
pub const MARK_STEPS: u64 = 90;
/// Ball positions kept for the trail.
pub const TRAIL_STEPS: usize = 120;

/// What a link gives the match (the browser's `?config=URL&blue=URL&yellow=URL&seed=N&game=N`),
/// its files already fetched: each with its name (the URL) and its bytes.
#[derive(Clone, Debug, Default)]
pub struct Setup {
    /// A config file (RON, gzipped or not); without one, the running config (live) or the
    /// default one (a re-simulation, as `eval` without `--config`).
    pub config: Option<(String, Vec<u8>)>,
    /// Policy files (JSON, gzipped or not).
    pub policies: PerTeam<Option<(String, Vec<u8>)>>,
    /// Robots per team (both), over the config's.
    pub team_size: Option<usize>,
    /// The seed, over the config's.
    pub seed: Option<u64>,
    /// Re-simulate this game (0-based) of the frozen, greedy match these define, the game
    /// `aspl-soccer eval --record all` records, and watch it as a replay; `None`: play them
    /// live.
    pub game: Option<u32>,
}

/// The app's model: the running match, the panel's draft config, speed and selection.
pub struct Front {
    session: Session,
    /// The config the panel edits. Live fields reach the match through [`Front::sync_live`];
    /// the rest on the next rebuild.
    pub draft: SimConfig,
    /// Stepping is paused.
    pub paused: bool,
    /// The speed.
    pub speed: Speed,
    /// The robot the inspector shows and the keys drive.
    pub selected: Option<RobotId>,
    /// The last file action's outcome, or the reason the draft is not applied.
    pub message: Option<Message>,
    /// The ball's recent positions, oldest first.
    pub trail: VecDeque<Vec2>,
    /// Recent kicks.
    pub kicks: VecDeque<KickMark>,
    /// Recent collisions.
    pub collisions: VecDeque<CollisionMark>,
    /// The frozen checkpoint evaluation of the training runs of the policies on the pitch:
    /// the embedded policies' `eval.csv`, or for a policy loaded from a run folder the rows
    /// of that folder's `eval.csv` for its side. A team whose policy has no such record (a
    /// fresh table, a file from elsewhere) has no rows.
    pub eval_curve: Vec<EvalRow>,
    /// The replay being watched, if one is open: the view and the panel show it instead of
    /// the live match, which waits.
    pub replay: Option<Player>,
    /// The game being recorded (its index), if recording.
    pub recording: Option<u32>,
    /// The last recording, when it was stopped without a path (the browser downloads it).
    pub recorded: Option<crate::replay::Replay>,
    /// A re-simulation under way ([`Front::set_up`]): one game a frame, then it is watched.
    rerun: Option<Rerun>,
    owed_steps: f64,
    pending_cycles: u32,
    frame: u64,
}

/// The fields of a config that a running match cannot change: they decide what is spawned,
/// the physics set-up, or the tables' shape.
fn structural(c: &SimConfig) -> SimConfig {
    SimConfig {
        potentials: Default::default(),
        rule: Default::default(),
        learning: crate::logic::qlearning::LearnConfig {
            h_max: c.learning.h_max,
            ..Default::default()
        },
        ..c.clone()
    }
}

impl Front {
    /// The app's first match: the default config with the embedded trained policies,
    /// learning on from where their training stopped (β at its end value): Boltzmann choice
    /// at the trained β stays close to the trained policy. Frozen greedy play ("train live"
    /// off) is varied by the world's noise alone.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn with_embedded_policies() -> Front {
        Front::with_trained_policies(PerTeam::from_fn(|t| {
            Ok(EMBEDDED_POLICIES[t.index()].to_vec())
        }))
    }

    /// The app's first match with the trained policies' files (gzipped or not, each or the
    /// reason it could not be had): a team whose file is missing or no longer fits the code
    /// starts untrained, and the match says so.
    pub fn with_trained_policies(files: PerTeam<Result<Vec<u8>, String>>) -> Front {
        let config = SimConfig::default();
        let loaded = PerTeam::from_fn(|t| {
            let file = files[t].as_ref().map_err(Clone::clone)?;
            let text = text_of(file).map_err(|e| e.to_string())?;
            parse_policy(&text, &config, t).map_err(|e| e.to_string())
        });
        let failed: Vec<String> = loaded
            .pairs()
            .filter_map(|(t, r)| r.as_ref().err().map(|e| format!("{}: {e}", t.name())))
            .collect();
        let ok = loaded.each_ref().map(Result::is_ok);
        let mut front =
            Front::new(config, loaded.map(Result::ok)).expect("the default config is valid");
        // The record belongs to the trained policies: only the teams that loaded keep it.
        front.eval_curve = parse_eval_csv(EMBEDDED_EVAL_CSV)
            .unwrap_or_default()
            .into_iter()
            .filter(|r| ok[r.team])
            .collect();
        if !failed.is_empty() {
            front.fail(format!(
                "the trained policies did not load, starting untrained ({})",
                failed.join("; ")
            ));
        }
        front
    }

    /// A match of `config`, starting from `policies` where given (fresh tables otherwise).
    pub fn new(
        config: SimConfig,
        policies: PerTeam<Option<TeamPolicy>>,
    ) -> Result<Front, ConfigError> {
        let draft = config.clone();
        let session = Session::new(config, policies, live_learning())?;
        let mut front = Front {
            session,
            draft,
            paused: false,
            speed: Speed::X1,
            selected: None,
            message: None,
            trail: VecDeque::new(),
            kicks: VecDeque::new(),
            collisions: VecDeque::new(),
            eval_curve: Vec::new(),
            replay: None,
            recording: None,
            recorded: None,
            rerun: None,
            owed_steps: 0.0,
            pending_cycles: 0,
            frame: 0,
        };
        front.selected = front.first_robot(Team::Blue);
        Ok(front)
    }

    /// The config the match runs with (a replay's own while one is open).
    pub fn config(&self) -> &SimConfig {
        match &self.replay {
            Some(p) => &p.replay.header.config,
            None => self.session.config(),
        }
    }

    /// The running match (read-only: the panel changes it through [`Front::apply`]).
    pub fn session(&self) -> &Session {
        &self.session
    }

    /// The match clock and score (a replay's, at its cursor, while one is open).
    pub fn clock(&self) -> Clock {
        match &self.replay {
            Some(p) => p.clock(),
            None => self.session.clock(),
        }
    }

    /// The current game's statistics so far.
    pub fn game_stats(&self) -> &GameStats {
        self.session.game_stats()
    }

    /// Every game finished since the match was built.
    pub fn log(&self) -> &[GameReport] {
        self.session.log()
    }

    /// The teams' tables (`None` for teams that do not learn).
    pub fn policies(&self) -> &PerTeam<Option<TeamPolicy>> {
        self.session.policies()
    }

    /// Whether a team learns.
    pub fn learning(&self, team: Team) -> bool {
        self.session.learning(team)
    }

    /// The resolved pitch (a replay's while one is open).
    pub fn pitch(&self) -> Pitch {
        match &self.replay {
            Some(p) => p.replay.header.config.pitch(),
            None => self.session.pitch(),
        }
    }

    /// Frames advanced so far (the clock of the kick and collision marks).
    pub fn frame(&self) -> u64 {
        self.frame
    }

    /// Physics steps run since the match was built.
    pub fn steps_total(&self) -> u64 {
        self.session.steps()
    }

    /// Applies one request. Failures (a bad file, an invalid config) end up in
    /// [`Front::message`], never in a panic, and leave the match as it was.
    pub fn apply(&mut self, action: UiAction) {
        match action {
            UiAction::NewGame => self.session.new_game(),
            UiAction::Rebuild => {
                self.rebuild();
            }
            UiAction::SetTeamSize(n) => {
                self.draft.blue.size = n;
                self.draft.yellow.size = n;
                self.rebuild();
            }
            UiAction::SetKind(team, kind) => {
                self.draft.team_mut(team).kind = kind;
                self.rebuild();
            }
            UiAction::SetSeed(seed) => {
                self.draft.seed = seed;
                self.rebuild();
            }
            UiAction::SetLearning(team, on) => self.session.set_learning(team, on),
            UiAction::SetPaused(p) => match &mut self.replay {
                Some(r) => {
                    // Play at the last frame starts again from the first.
                    if !p && r.cursor() + 1 >= r.len() {
                        r.seek(0);
                    }
                    r.playing = !p && r.len() > 1;
                }
                None => self.paused = p,
            },
            UiAction::StepCycle => match &mut self.replay {
                Some(r) => r.step(1),
                None => self.pending_cycles += 1,
            },
            UiAction::SetSpeed(s) => match &mut self.replay {
                Some(r) => r.speed = s.factor().unwrap_or(64.0),
                None => {
                    self.speed = s;
                    self.owed_steps = 0.0;
                }
            },
            UiAction::ResetWeights => self.draft.potentials = Default::default(),
            UiAction::ResetRule => self.draft.rule = Default::default(),
            UiAction::ResetLearning => {
                self.draft.learning = crate::logic::qlearning::LearnConfig {
                    h_max: self.draft.learning.h_max,
                    ..Default::default()
                };
            }
            UiAction::LoadConfig(path) => match std::fs::read(&path) {
                Ok(bytes) => self.load_config_bytes(&path.display().to_string(), &bytes),
                Err(e) => self.fail(format!("cannot read {}: {e}", path.display())),
            },
            UiAction::LoadConfigBytes(name, bytes) => self.load_config_bytes(&name, &bytes),
            UiAction::SaveConfig(path) => {
                let r = write_atomic(&path, self.config().to_ron().as_bytes());
                self.report(r.map(|()| format!("saved the config to {}", path.display())));
            }
            UiAction::LoadPolicy(team, path) => match std::fs::read(&path) {
                Ok(bytes) => {
                    if self.load_policy_bytes(team, &path.display().to_string(), &bytes) {
                        // A policy from a run folder brings that run's checkpoint record.
                        let rows = std::fs::read_to_string(path.with_file_name(EVAL_FILE))
                            .ok()
                            .and_then(|t| parse_eval_csv(&t).ok())
                            .unwrap_or_default();
                        self.eval_curve
                            .extend(rows.into_iter().filter(|r| r.team == team));
                    }
                }
                Err(e) => self.fail(format!("cannot read {}: {e}", path.display())),
            },
            UiAction::LoadPolicyBytes(team, name, bytes) => {
                self.load_policy_bytes(team, &name, &bytes);
            }
            UiAction::SavePolicy(team, path) => match self.policy_json(team) {
                Some(json) => {
                    let r = write_atomic(&path, json.as_bytes());
                    self.report(r.map(|()| {
                        format!("saved the {} policy to {}", team.name(), path.display())
                    }));
                }
                None => self.fail(format!(
                    "{} is {}, which has no policy to save",
                    team.name(),
                    self.config().team(team).kind.name()
                )),
            },
            UiAction::ForgetPolicy(team) => self.session.replace_policy(team, None),
            UiAction::Select(id) => self.selected = id,
            UiAction::SelectNext => {
                let team = self.selected.map_or(Team::Blue, |id| id.team);
                let size = self.config().team(team).size as u8;
                let next = self.selected.map_or(1, |id| id.number % size + 1);
                self.selected = Some(RobotId { team, number: next });
            }
            UiAction::PlaceBall(at) => {
                if self.replay.is_none() {
                    self.session.place_ball(at);
                    self.trail.clear();
                }
            }
            UiAction::Drive { drive, kick } => {
                if self.replay.is_none() {
                    self.session.drive(self.selected, drive, kick);
                }
            }
            UiAction::OpenReplay(path) => match std::fs::read(&path) {
                Ok(bytes) => self.open_replay(path.display().to_string(), &bytes),
                Err(e) => self.fail(format!("cannot read {}: {e}", path.display())),
            },
            UiAction::OpenReplayBytes(name, bytes) => self.open_replay(name, &bytes),
            UiAction::CloseReplay => {
                self.replay = None;
                self.rerun = None;
                self.fit_selection();
            }
            UiAction::SeekReplay(i) => {
                if let Some(r) = &mut self.replay {
                    r.seek(i);
                }
            }
            UiAction::StepBack => {
                if let Some(r) = &mut self.replay {
                    r.step(-1);
                }
            }
            UiAction::NextGoal | UiAction::NextShot | UiAction::PreviousGoal => {
                if let Some(r) = &mut self.replay {
                    let moved = match action {
                        UiAction::NextGoal => r.next_event(false),
                        UiAction::NextShot => r.next_event(true),
                        _ => r.previous_goal(),
                    };
                    if !moved {
                        let what = match action {
                            UiAction::NextShot => "no goal or shot after this cycle",
                            UiAction::NextGoal => "no goal after this cycle",
                            _ => "no goal before this cycle",
                        };
                        self.message = Some(Message {
                            text: what.into(),
                            error: false,
                        });
                    }
                }
            }
            UiAction::SetReplaySpeed(s) => {
                if let Some(r) = &mut self.replay {
                    r.speed = s.clamp(0.05, 1000.0);
                }
            }
            UiAction::StartRecording => {
                if self.replay.is_none() && self.recording.is_none() {
                    self.session.start_recording();
                    self.recording = Some(self.session.clock().game);
                    self.message = Some(Message {
                        text: format!(
                            "recording game {} (until it ends or you stop)",
                            self.session.clock().game + 1
                        ),
                        error: false,
                    });
                }
            }
            UiAction::StopRecording(path) => self.stop_recording(path),
        }
    }

    /// Sets up what a link gives ([`Setup`]): loads the config and policies into the live
    /// match, or starts re-simulating a game of them. What is wrong (a file that is not a
    /// config or a policy, a policy that does not fit, a bad override) is a message, and then
    /// nothing changes.
    pub fn set_up(&mut self, s: Setup) {
        if let Err(e) = self.try_set_up(s) {
            self.fail(e);
        }
    }

    fn try_set_up(&mut self, s: Setup) -> Result<(), String> {
        let mut config = match &s.config {
            Some((name, bytes)) => {
                let text = text_of(bytes).map_err(|e| format!("cannot read {name}: {e}"))?;
                SimConfig::from_ron(&text).map_err(|e| format!("{name}: {e}"))?
            }
            None if s.game.is_some() => SimConfig::default(),
            None => self.draft.clone(),
        };
        if let Some(n) = s.team_size {
            config.blue.size = n;
            config.yellow.size = n;
        }
        if let Some(seed) = s.seed {
            config.seed = seed;
        }
        config.validate().map_err(|e| e.to_string())?;
        let mut policies = PerTeam::new(None, None);
        for (team, p) in s.policies.pairs() {
            if let Some((name, bytes)) = p {
                let policy = read_policy(&config, team, name, bytes).map_err(|e| e.to_string())?;
                policies[team] = Some((name.clone(), policy));
            }
        }
        let names: Vec<&str> = s
            .config
            .iter()
            .map(|(n, _)| n.as_str())
            .chain(s.policies.iter().flatten().map(|(n, _)| n.as_str()))
            .collect();
        if let Some(game) = s.game {
            let seed = config.seed;
            let rerun = Rerun::new(config, policies, game).map_err(|e| e.to_string())?;
            self.replay = None;
            self.rerun = Some(rerun);
            self.message = Some(Message {
                text: format!("re-simulating game {} of seed {seed}…", game + 1),
                error: false,
            });
            return Ok(());
        }
        let before = std::mem::replace(&mut self.draft, config);
        if !self.rebuild() {
            // rebuild's message says why; the match and the panel stay as they were.
            self.draft = before;
            return Ok(());
        }
        for (team, p) in Team::BOTH.into_iter().zip(policies.0) {
            if let Some((_, p)) = p {
                self.session.replace_policy(team, Some(p));
                self.eval_curve.retain(|r| r.team != team);
            }
        }
        self.message = Some(Message {
            text: if names.is_empty() {
                "set up the match from the link".to_string()
            } else {
                format!("loaded {}", names.join(", "))
            },
            error: false,
        });
        Ok(())
    }

    /// Whether a re-simulation is under way, and its (games played, game shown).
    pub fn rerun_progress(&self) -> Option<(u32, u32)> {
        self.rerun.as_ref().map(|r| (r.played(), r.game()))
    }

    /// Plays the re-simulation under way until `deadline`; once its game is over, it is
    /// watched.
    fn step_rerun(&mut self, deadline: Instant) {
        let Some(rerun) = &mut self.rerun else {
            return;
        };
        match rerun.step(Some(deadline)) {
            Some(replay) => {
                self.rerun = None;
                self.watch("the re-simulation".to_string(), replay);
            }
            None => {
                let (played, game) = (rerun.played(), rerun.game());
                self.message = Some(Message {
                    text: format!(
                        "re-simulating: played {played} of the {game} games before game {}…",
                        game + 1
                    ),
                    error: false,
                });
            }
        }
    }

    /// Opens a replay file's bytes; a broken file is a message and changes nothing.
    fn open_replay(&mut self, name: String, bytes: &[u8]) {
        match crate::replay::Replay::read(bytes) {
            Ok(r) => self.watch(name, r),
            Err(e) => self.fail(format!("cannot open {name}: {e}")),
        }
    }

    /// Watches replay `r` (named `name` in the messages) instead of the live match, from its
    /// first frame, paused. One without frames is refused with a message.
    pub fn watch(&mut self, name: String, r: crate::replay::Replay) {
        if r.frames.is_empty() {
            self.fail(format!("{name}: the replay has no frames"));
            return;
        }
        // A replay opened (by the person, or a re-simulation's own) ends any re-simulation.
        self.rerun = None;
        self.pending_cycles = 0;
        let h = &r.header;
        self.message = Some(Message {
            text: format!(
                "opened {name}: game {} of seed {}, {} v {}, {} frames",
                h.game + 1,
                h.seed,
                h.config.blue.size,
                h.config.yellow.size,
                r.frames.len()
            ),
            error: false,
        });
        self.replay = Some(Player::new(name, r));
        self.fit_selection();
    }

    /// Ends a recording: the frames of the game it began in become a replay, saved to `path`
    /// or kept in [`Front::recorded`].
    fn stop_recording(&mut self, path: Option<std::path::PathBuf>) {
        let Some(game) = self.recording.take() else {
            return;
        };
        let mut frames = self.session.stop_recording();
        // Only the game the recording began in (a fast frame may run into the next one).
        if let Some(cut) = frames.windows(2).position(|w| w[1].cycle <= w[0].cycle) {
            frames.truncate(cut + 1);
        }
        if frames.is_empty() {
            self.fail("nothing was recorded yet (no decision cycle ran)".into());
            return;
        }
        let c = self.session.config();
        let teams = PerTeam::from_fn(|t| {
            let tables = self.session.policies()[t]
                .as_ref()
                .map(|p| ("the app".to_string(), p.games_trained));
            crate::replay::TeamInfo::of(c, t, self.session.learning(t), tables)
        });
        let replay = crate::replay::Replay::of_game(c, game, teams, frames);
        let n = replay.frames.len();
        match path {
            Some(path) => {
                let r = replay.save(&path);
                self.report(r.map(|()| format!("saved {n} recorded cycles to {}", path.display())));
            }
            None => {
                self.recorded = Some(replay);
                self.message = Some(Message {
                    text: format!("recorded {n} cycles"),
                    error: false,
                });
            }
        }
    }

    /// The policy file text of a team, as `train` writes it.
    pub fn policy_json(&self, team: Team) -> Option<String> {
        self.policies()[team]
            .as_ref()
            .map(|p| p.to_json(&self.config().state))
    }

    /// Copies the draft's weights, rule ε and learning rates into the running match if the
    /// draft is valid (they take effect on the next decision cycle). Returns whether the
    /// draft also changes something that needs a rebuild.
    pub fn sync_live(&mut self) -> bool {
        match self.session.update_live(&self.draft) {
            Ok(true) => self.clear_error(),
            Ok(false) => {}
            Err(e) => self.fail(format!("not applied: {e}")),
        }
        structural(&self.draft) != structural(self.config())
    }

    /// Advances the match for one frame that took `real_dt` of wall time: at a fixed speed
    /// by the steps that time is worth, at [`Speed::Max`] until `budget` is spent. Returns
    /// the physics steps run.
    pub fn advance(&mut self, real_dt: Duration, budget: Duration) -> u32 {
        self.frame += 1;
        if self.rerun.is_some() {
            self.step_rerun(Instant::now() + budget);
            return 0;
        }
        if let Some(r) = &mut self.replay {
            r.advance(real_dt);
            return 0;
        }
        let per_cycle = self.config().steps_per_cycle;
        let target = if self.pending_cycles > 0 {
            let n = self.pending_cycles * per_cycle;
            self.pending_cycles = 0;
            self.owed_steps = 0.0;
            Some(n)
        } else if self.paused {
            self.owed_steps = 0.0;
            Some(0)
        } else if let Some(f) = self.speed.factor() {
            let hz = f64::from(self.config().physics_hz);
            self.owed_steps =
                (self.owed_steps + real_dt.as_secs_f64() * hz * f).min(MAX_OWED_S * hz * f);
            let n = self.owed_steps.floor();
            self.owed_steps -= n;
            Some(n as u32)
        } else {
            None
        };
        // Even at a fixed speed, a frame never simulates for longer than its budget.
        self.run(target, Some(Instant::now() + budget))
    }

    /// Runs `steps` physics steps at once, whatever the speed (tests, benchmarks).
    pub fn run_steps(&mut self, steps: u32) {
        self.run(Some(steps), None);
    }

    /// The stepping behind [`Front::advance`] and [`Front::run_steps`]: up to `limit` steps
    /// (unbounded if `None`), stopping at the first cycle boundary past `deadline`, recording
    /// what each step leaves for the view, and expiring old marks.
    fn run(&mut self, limit: Option<u32>, deadline: Option<Instant>) -> u32 {
        let frame = self.frame;
        let (trail, kicks, collisions) = (&mut self.trail, &mut self.kicks, &mut self.collisions);
        let done = self.session.step_until(limit, deadline, |s| {
            record_step(s, frame, trail, kicks, collisions);
        });
        // A recording ends with its game; the desktop saves it where the panel says.
        if let Some(game) = self.recording
            && self.session.clock().game != game
        {
            self.stop_recording(None);
        }
        let step = self.session.steps();
        self.kicks
            .retain(|k| frame - k.frame < MARK_FRAMES && step - k.step < MARK_STEPS);
        self.collisions.retain(|c| {
            frame - c.frame < MARK_FRAMES * 2 / 3 && step - c.step < MARK_STEPS * 2 / 3
        });
        done
    }

    /// Every robot as the view draws it, in canonical order (a replay's at its cursor).
    pub fn robots(&mut self) -> Vec<RobotView> {
        match &self.replay {
            Some(p) => p.robots(),
            None => self.session.robots(),
        }
    }

    /// The ball's position.
    pub fn ball(&mut self) -> Vec2 {
        match &self.replay {
            Some(p) => p.ball(),
            None => self.session.ball(),
        }
    }

    /// The inspector's view of robot `id` (none in a replay: tables are not recorded).
    pub fn inspect(&mut self, id: RobotId) -> Option<Inspection> {
        match self.replay {
            Some(_) => None,
            None => self.session.inspect(id),
        }
    }

    fn first_robot(&self, team: Team) -> Option<RobotId> {
        (self.config().team(team).size > 0).then_some(RobotId { team, number: 1 })
    }

    /// Keeps the selection if that robot is on the pitch shown (a replay's, or the match's),
    /// else selects Blue's first robot.
    fn fit_selection(&mut self) {
        let c = self.config();
        if self
            .selected
            .is_none_or(|id| usize::from(id.number) > c.team(id.team).size)
        {
            self.selected = self.first_robot(Team::Blue);
        }
    }

    /// Shows a failure in the panel.
    pub fn fail(&mut self, text: String) {
        self.message = Some(Message { text, error: true });
    }

    /// After a change that took effect, an earlier error no longer describes the match.
    fn clear_error(&mut self) {
        if self.message.as_ref().is_some_and(|m| m.error) {
            self.message = None;
        }
    }

    /// Shows what happened (or why not) in the panel.
    pub fn report<E: std::fmt::Display>(&mut self, r: Result<String, E>) {
        self.message = Some(match r {
            Ok(text) => Message { text, error: false },
            Err(e) => Message {
                text: e.to_string(),
                error: true,
            },
        });
    }

    fn load_config_bytes(&mut self, what: &str, bytes: &[u8]) {
        match text_of(bytes) {
            Ok(text) => self.load_config_text(&text, what),
            Err(e) => self.fail(format!("cannot read {what}: {e}")),
        }
    }

    /// Loads a policy file's bytes into `team`; true when it replaced the team's tables.
    fn load_policy_bytes(&mut self, team: Team, what: &str, bytes: &[u8]) -> bool {
        match text_of(bytes) {
            Ok(text) => self.load_policy_text(team, &text, what),
            Err(e) => {
                self.fail(format!("cannot read {what}: {e}"));
                false
            }
        }
    }

    fn load_config_text(&mut self, text: &str, what: &str) {
        match SimConfig::from_ron(text) {
            Ok(c) => {
                self.draft = c;
                if self.rebuild() {
                    self.message = Some(Message {
                        text: format!("loaded {what}"),
                        error: false,
                    });
                }
            }
            Err(e) => self.fail(format!("{what}: {e}")),
        }
    }

    /// Loads a policy file's text into `team`; true when it replaced the team's tables
    /// (whose old checkpoint record is then dropped).
    fn load_policy_text(&mut self, team: Team, text: &str, what: &str) -> bool {
        let c = self.config();
        let t = c.team(team);
        if !t.kind.learns() {
            let kind = t.kind;
            self.fail(format!(
                "{} is {kind}; choose aspl or q to load a policy",
                team.name()
            ));
            return false;
        }
        match parse_policy(text, c, team) {
            Ok(p) => {
                let games = p.games_trained;
                self.session.replace_policy(team, Some(p));
                self.eval_curve.retain(|r| r.team != team);
                self.message = Some(Message {
                    text: format!("loaded {what} into {} ({games} games trained)", team.name()),
                    error: false,
                });
                true
            }
            Err(e) => {
                self.fail(format!("cannot load {what}: {e}"));
                false
            }
        }
    }

    /// Builds a new match from the draft, keeping each team's policy where it still fits
    /// and each team's learning switch. Returns whether the new match stands; on success an
    /// earlier error no longer applies and is cleared.
    fn rebuild(&mut self) -> bool {
        // `build_sim` validates the draft: an invalid one ends in the `Err` arm below.
        let config = self.draft.clone();
        let old = self.policies().clone();
        let keep = PerTeam::from_fn(|t| {
            let (was, now) = (self.config().team(t), config.team(t));
            let fits = was.kind == now.kind
                && (now.kind != TeamKind::Aspl || was.size == now.size)
                && self.config().state == config.state;
            old[t].clone().filter(|_| fits)
        });
        let kept = keep.each_ref().map(Option::is_some);
        let learning = PerTeam::from_fn(|t| self.learning(t));
        match Session::new(config, keep, live_learning()) {
            Ok(session) => {
                self.session = session;
                self.recording = None;
                self.eval_curve.retain(|r| kept[r.team]);
                self.trail.clear();
                self.kicks.clear();
                self.collisions.clear();
                for t in Team::BOTH {
                    self.session.set_learning(t, learning[t]);
                }
                self.fit_selection();
                self.clear_error();
                true
            }
            Err(e) => {
                self.fail(format!("not applied: {e}"));
                false
            }
        }
    }
}

/// The app's learning set-up: both teams learn (the panel switches them), and β continues
/// from where the policies' training stopped.
fn live_learning() -> Learning {
    Learning {
        on: PerTeam::new(true, true),
        schedule: BetaSchedule::ContinueTrained,
    }
}

/// Records what one physics step left for the view: the ball's trail, kicks, collisions.
fn record_step(
    s: &StepView,
    frame: u64,
    trail: &mut VecDeque<Vec2>,
    kicks: &mut VecDeque<KickMark>,
    collisions: &mut VecDeque<CollisionMark>,
) {
    let step = s.step;
    for k in s.kicks {
        kicks.push_back(KickMark {
            at: k.from,
            velocity: k.velocity,
            team: k.by.team,
            pass: matches!(k.class, KickClass::Pass { .. }),
            frame,
            step,
        });
    }
    for &at in s.collisions {
        collisions.push_back(CollisionMark { at, frame, step });
    }
    while kicks.len() > MAX_MARKS {
        kicks.pop_front();
    }
    while collisions.len() > MAX_MARKS {
        collisions.pop_front();
    }
    trail.push_back(s.ball);
    if trail.len() > TRAIL_STEPS {
        trail.pop_front();
    }
}
